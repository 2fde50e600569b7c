// vislight, Gouraud and flat program: fragment stage declarations (at VTK's Normal::Dec tag).
//   mat3 vlFaceToObject, vlFaceNormalMatrix   flat: n = B * normalize(A * face)
in vec3 vlPosOrColor;
