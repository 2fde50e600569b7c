  // vislight vertex stage (inserted at VTK's Light::Impl tag): world position and normal,
  // and, for Gouraud shading, the colour lit at this vertex.
  vlPosRel = (vlModelRel * vertexMC).xyz;
  vlPosMC = vertexMC.xyz;
  vlNormal = vlNormalMatrix * normalMC;
  vlFront = vec3(0.0);
  vlBack = vec3(0.0);
  if (vlInterp == 1)
  {
    vec3 a, d, s;
    vlFront = vlShade(vlNormal, vlPosRel, a, d, s);
    vlBack = vlShade(-vlNormal, vlPosRel, a, d, s);
    if (vlModel != 3)
    {
      // fixed-function OpenGL clamps vertex colours; the lecture interpolates raw brightness
      vlFront = clamp(vlFront, 0.0, 1.0);
      vlBack = clamp(vlBack, 0.0, 1.0);
    }
  }
