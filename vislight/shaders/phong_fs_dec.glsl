// vislight, Phong shading program: fragment stage declarations (at VTK's Normal::Dec tag).
//   float vlFrontSign   -1 when M mirrors (det < 0): the winding, and gl_FrontFacing, flip
//   float vlTwoSided    1: two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE)
in vec3 vlPos;
in vec3 vlNormal;
