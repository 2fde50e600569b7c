// vislight vertex stage: declarations (inserted at VTK's Normal::Dec tag).
// The model matrix is ours, not VTK's normalMatrix: vlNormalMatrix is inverse(M)^T
// (via cofactors) or the naive mat3(M), as the scene's normal_matrix says.
//   mat4 vlModelRel      camera-relative model matrix, T(-eye) * M
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
//   float vlFrontSign    -1 when M mirrors (det < 0): the winding, and so gl_FrontFacing, flip

out vec3 vlPosRel;    // camera-relative world position
out vec3 vlPosMC;     // object-space position (flat shading differentiates it)
out vec3 vlNormal;    // world-space normal, not normalised (the lecture model wants it so)
out vec3 vlFront;     // Gouraud colour for the front side
out vec3 vlBack;      // Gouraud colour for the back side (two-sided lighting)
