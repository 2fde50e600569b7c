    // vislight, Phong shading program: geometry stage (at VTK's Light::Impl tag, per vertex i)
    vlPosGSOut = vlPosVSOut[i];
    vlNormalGSOut = vlNormalVSOut[i];
