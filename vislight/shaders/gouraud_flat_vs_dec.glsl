// vislight, Gouraud and flat program (interpolation = "vertex" or "flat"), vertex stage
// declarations (inserted at VTK's Normal::Dec tag). vlInterp picks the mode.
//   mat4 vlViewToRel     view space -> camera-relative world space, T(-eye) * inverse(V)
//                        (as in phong_vs_dec.glsl: the position is VTK's view-space one)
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
#ifdef VL_DATA_COLOR_CELL
// cell colours, vertex mode: the colour is the cell's, known per fragment only, so the
// vertex stage passes the light sums (vlPosOrColor, vlBackColor: ambient + diffuse, front
// and back) and these (specular), and the fragment stage multiplies
out vec3 vlSpec;
out vec3 vlBackSpec;
#endif
#ifdef VL_DATA_COLOR_TEXTURE
// point scalars through VTK's colour texture (InterpolateScalarsBeforeMapping): the
// vertex stage looks its vertex's colour up there (VTK declares it for the fragment stage)
uniform sampler2D colortexture;
#endif
