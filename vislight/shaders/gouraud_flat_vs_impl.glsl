  // vislight, Gouraud and flat program: vertex stage (inserted at VTK's Light::Impl tag)
  {
    vec3 vlPos = (vlModelRel * vertexMC).xyz;
    vec3 n = vlNormalMatrix * normalMC;
    if (vlTwoSided > 0.5 && dot(n, vlPos) > 0.0) { n = -n; }
    vec3 a, d, s;
    vec3 c = vlShade(n, vlPos, a, d, s);
    // fixed-function OpenGL clamps vertex colours; the lecture interpolates raw brightness
    c = vlModel == 3 ? c : clamp(c, 0.0, 1.0);
    vlPosOrColor = vlInterp == 1 ? c : vlPos;
  }
