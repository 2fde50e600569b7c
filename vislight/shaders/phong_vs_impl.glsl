  // vislight, Phong shading program: vertex stage (inserted at VTK's Light::Impl tag)
  vlPos = (vlModelRel * vertexMC).xyz;
  vlNormal = vlNormalMatrix * normalMC;
