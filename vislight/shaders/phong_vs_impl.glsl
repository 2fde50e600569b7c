  // vislight, Phong shading program: vertex stage (inserted at VTK's Light::Impl tag).
  // The position is VTK's own view-space one (vertexVCVSOutput = MCVCMatrix * vertexMC,
  // which undoes any shift and scale VTK stored the points with) taken to camera-relative
  // world space.
  vlPos = (vlViewToRel * vertexVCVSOutput).xyz;
  vlNormal = vlNormalMatrix * normalMC;
