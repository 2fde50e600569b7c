  // vislight, Gouraud and flat program: fragment stage (replaces VTK's Light::Impl tag).
  // A software rasteriser runs both sides of a branch, so both modes are computed and the
  // result is selected.
  //
  // flat: one normal per face: the true normal of the transformed face, taken to object
  // space (A = M^T) and back through the scene's normal matrix (B), as the vertex normals
  // are: B * normalize(A * face) has the face's direction for "inverse-transpose" and is
  // the naive M * (object-space face normal) for "model". The face normal from the
  // derivatives faces the eye: a back face keeps it two-sided, and turns it round
  // one-sided (lit as its front, as OpenGL does).
  bool vlFrontFace = gl_FrontFacing == (vlFrontSign > 0.0);
  vec3 vlFace = cross(dFdx(vlPosOrColor), dFdy(vlPosOrColor));
  vlFace = dot(vlFace, vlPosOrColor) > 0.0 ? -vlFace : vlFace;
  vlFace = (vlFrontFace || vlTwoSided > 0.5) ? vlFace : -vlFace;
  vec3 vlN = vlFaceNormalMatrix * vlSafeNormalize(vlFaceToObject * vlFace);
#ifdef VL_DATA_COLOR
  // colour by data: flat lights the face with the fragment's colour, as VTK's flat does
  vec3 vlDataColor = vlFragmentDataColor;
  vec3 vlAD, vlSP;
  vlShadeParts(vlN, vlPosOrColor, vlAD, vlSP);
  vec3 vlColor = vlWithColor(vlAD, vlSP, vlDataColor);
#else
  vec3 vlColor = vlShade(vlN, vlPosOrColor);
#endif
  // vertex (Gouraud): the colour was lit at the vertices and interpolated; the front or
  // the back one, by facing (GL_LIGHT_MODEL_TWO_SIDE)
#ifdef VL_DATA_COLOR_CELL
  // cell colours: the light sums were interpolated, the cell's colour multiplies them
  vec3 vlLit = vlWithColor(vlFrontFace ? vlPosOrColor : vlBackColor,
                           vlFrontFace ? vlSpec : vlBackSpec, vlDataColor);
  vlColor = vlInterp == 1 ? vlLit : vlColor;
#else
  vlColor = vlInterp == 1 ? (vlFrontFace ? vlPosOrColor : vlBackColor) : vlColor;
#endif
  fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
