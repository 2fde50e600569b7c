// vislight vertex stage: declarations (inserted at VTK's Normal::Dec tag).
// Normals go through OUR normal matrix, not VTK's normalMatrix: vlNormalMatrix is
// inverse(M)^T (via cofactors) or the naive mat3(M), as the scene's normal_matrix says.
//   mat4 vlModelRel      camera-relative model matrix, T(-eye) * M
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
//   float vlTwoSided     1 for open surfaces: Gouraud lights the side that faces the eye
//
// Two varyings only, as many as VTK's own Phong uses (on a software rasteriser each one
// costs set-up per triangle, which dominates a 1M-triangle frame):
//   flat, fragment: vlPosOrColor = camera-relative position, vlNormal = world normal
//   vertex:         vlPosOrColor = the colour lit at the vertex
out vec3 vlPosOrColor;
out vec3 vlNormal;
