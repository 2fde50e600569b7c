// vislight fragment stage: declarations (inserted at VTK's Normal::Dec tag).
// See vertex_dec.glsl for what the two varyings carry in each interpolation mode.
//   mat3 vlFaceToObject, vlFaceNormalMatrix   flat shading: n = B * normalize(A * face)
//   float vlFrontSign   -1 when M mirrors (det < 0): the winding, and gl_FrontFacing, flip
in vec3 vlPosOrColor;
in vec3 vlNormal;
