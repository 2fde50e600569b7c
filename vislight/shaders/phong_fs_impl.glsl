  // vislight, Phong shading program: fragment stage (replaces VTK's Light::Impl tag).
  // The normal is interpolated and lit here; back faces are lit from behind (two-sided).
  bool vlFrontFace = gl_FrontFacing == (vlFrontSign > 0.0);
  vec3 vlA, vlD, vlS;
  vec3 vlColor = vlShade(vlFrontFace ? vlNormal : -vlNormal, vlPos, vlA, vlD, vlS);
  fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
