// vislight, Gouraud and flat program (interpolation = "vertex" or "flat"), vertex stage
// declarations (inserted at VTK's Normal::Dec tag). vlInterp picks the mode.
//   mat4 vlModelRel      camera-relative model matrix, T(-eye) * M (set every frame)
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
//   float vlTwoSided     1 for open surfaces: Gouraud lights the side that faces the eye
//
// One varying, whose meaning depends on the mode:
//   flat:   the camera-relative position (the fragment stage differentiates it)
//   vertex: the colour lit at the vertex (Gouraud interpolates colours, not normals)
out vec3 vlPosOrColor;
