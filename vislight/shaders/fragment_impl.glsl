  // vislight fragment stage (replaces VTK's Light::Impl tag).
  bool vlFrontFace = gl_FrontFacing == (vlFrontSign > 0.0);
  vec3 vlColor;
  if (vlInterp == 1)
  {
    // Gouraud: the colour was lit at the vertices and interpolated
    vlColor = vlFrontFace ? vlFront : vlBack;
  }
  else
  {
    vec3 n;
    if (vlInterp == 0)
    {
      // flat: one normal per face: the object-space unit face normal through our normal
      // matrix, oriented like the transformed face as seen from the eye (two-sided)
      vec3 faceMC = cross(dFdx(vlPosMC), dFdy(vlPosMC));
      vec3 faceWC = cross(dFdx(vlPosRel), dFdy(vlPosRel));
      if (dot(faceWC, vlPosRel) > 0.0) { faceWC = -faceWC; }
      n = vlNormalMatrix * vlSafeNormalize(faceMC);
      if (dot(n, faceWC) < 0.0) { n = -n; }
    }
    else
    {
      // fragment (Phong shading): the interpolated normal, lit here
      n = vlFrontFace ? vlNormal : -vlNormal;
    }
    vec3 a, d, s;
    vlColor = vlShade(n, vlPosRel, a, d, s);
  }
  fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
