// vislight, Gouraud and flat program: fragment stage declarations (at VTK's Normal::Dec tag).
//   mat3 vlFaceToObject, vlFaceNormalMatrix   flat: n = B * normalize(A * face)
//   float vlFrontSign   -1 when M mirrors (det < 0): the winding, and gl_FrontFacing, flip
//   float vlTwoSided    1: two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE)
in vec3 vlPosOrColor;
in vec3 vlBackColor;
#ifdef VL_DATA_COLOR_CELL
in vec3 vlSpec;
in vec3 vlBackSpec;
#endif
