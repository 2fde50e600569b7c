// vislight, Gouraud and flat program (interpolation = "vertex" or "flat"), vertex stage
// declarations (inserted at VTK's Normal::Dec tag). vlInterp picks the mode.
//   mat4 vlModelRel      camera-relative model matrix, T(-eye) * M (set every frame)
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
//   float vlTwoSided     1: two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE)
//
// Two varyings, whose meaning depends on the mode:
//   flat:   vlPosOrColor is the camera-relative position (the fragment stage
//           differentiates it); vlBackColor is unused
//   vertex: the front and the back colour lit at the vertex (Gouraud interpolates colours,
//           not normals); the fragment stage picks one by facing, as fixed-function GL does
out vec3 vlPosOrColor;
out vec3 vlBackColor;
