  // vislight vertex stage (inserted at VTK's Light::Impl tag): the world position and
  // normal, or, for Gouraud shading, the colour lit at this vertex.
  {
    vec3 vlPos = (vlModelRel * vertexMC).xyz;
    vlNormal = vlNormalMatrix * normalMC;
    vlPosOrColor = vlPos;
    if (vlInterp == 1)
    {
      vec3 n = vlNormal;
      if (vlTwoSided > 0.5 && dot(n, vlPos) > 0.0) { n = -n; }
      vec3 a, d, s;
      vec3 c = vlShade(n, vlPos, a, d, s);
      // fixed-function OpenGL clamps vertex colours; the lecture interpolates raw brightness
      vlPosOrColor = vlModel == 3 ? c : clamp(c, 0.0, 1.0);
    }
  }
