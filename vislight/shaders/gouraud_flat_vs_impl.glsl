  // vislight, Gouraud and flat program: vertex stage (inserted at VTK's Light::Impl tag)
  {
    vec3 vlPos = (vlModelRel * vertexMC).xyz;
    vec3 n = vlNormalMatrix * normalMC;
    // front: lit with the normal; back: with the negated normal when two-sided, else
    // with the normal too (one-sided GL lights a back face as its front)
    vec3 c = vlShade(n, vlPos);
    vec3 b = vlShade(vlTwoSided > 0.5 ? -n : n, vlPos);
    // fixed-function OpenGL clamps vertex colours; the lecture interpolates raw brightness
    c = vlModel == 3 ? c : clamp(c, 0.0, 1.0);
    b = vlModel == 3 ? b : clamp(b, 0.0, 1.0);
    vlPosOrColor = vlInterp == 1 ? c : vlPos;
    vlBackColor = b;
  }
