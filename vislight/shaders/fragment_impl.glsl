  // vislight fragment stage (replaces VTK's Light::Impl tag).
  // The three modes are selected, not branched: a software rasteriser runs both sides of a
  // branch anyway, so the code is kept short for each.
  vec3 p = vlPosOrColor;
  // flat: the true normal of the transformed face, facing the eye, then taken to object
  // space and through the scene's normal matrix: B * normalize(A * face) is the face itself
  // for "inverse-transpose" (A = B = I) and the naive M * (object-space face normal) for
  // "model" (A = M^T, B = M).
  vec3 face = cross(dFdx(p), dFdy(p));
  face = dot(face, p) > 0.0 ? -face : face;
  vec3 nFlat = vlFaceNormalMatrix * vlSafeNormalize(vlFaceToObject * face);
  // fragment (Phong shading): the interpolated normal, two-sided
  bool vlFrontFace = gl_FrontFacing == (vlFrontSign > 0.0);
  vec3 nSmooth = vlFrontFace ? vlNormal : -vlNormal;
  vec3 a, d, s;
  vec3 vlColor = vlShade(vlInterp == 0 ? nFlat : nSmooth, p, a, d, s);
  // vertex (Gouraud): the colour was lit at the vertices and interpolated
  vlColor = vlInterp == 1 ? vlPosOrColor : vlColor;
  fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
