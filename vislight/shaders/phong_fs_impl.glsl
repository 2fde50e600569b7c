  // vislight, Phong shading program: fragment stage (replaces VTK's Light::Impl tag).
  // The normal is interpolated and lit here. Two-sided (vlTwoSided = 1), a back face is lit
  // with the negated normal; one-sided, with the front normal (as OpenGL does).
  bool vlFrontFace = gl_FrontFacing == (vlFrontSign > 0.0);
  vec3 vlN = (vlFrontFace || vlTwoSided < 0.5) ? vlNormal : -vlNormal;
#ifdef VL_DATA_COLOR
  // colour by data: the colour VTK mapped for this fragment multiplies ka and kd
  vec3 vlAD, vlSP;
  vlShadeParts(vlN, vlPos, vlAD, vlSP);
  vec3 vlColor = vlWithColor(vlAD, vlSP, vlFragmentDataColor);
#else
  vec3 vlColor = vlShade(vlN, vlPos);
#endif
  fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
