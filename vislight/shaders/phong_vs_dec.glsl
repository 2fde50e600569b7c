// vislight, Phong shading program (interpolation = "fragment"), vertex stage declarations
// (inserted at VTK's Normal::Dec tag).
//
// Normals go through OUR normal matrix, not VTK's normalMatrix: vlNormalMatrix is
// inverse(M)^T (via cofactors) or the naive mat3(M), as the scene's normal_matrix says.
//   mat4 vlModelRel      camera-relative model matrix, T(-eye) * M (set every frame)
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
out vec3 vlPos;      // camera-relative world position
out vec3 vlNormal;   // world-space normal, not normalised (the lecture model uses it as is)
