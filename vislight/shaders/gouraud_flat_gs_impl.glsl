    // vislight, Gouraud and flat program: geometry stage (at VTK's Light::Impl tag, vertex i)
    vlPosOrColorGSOut = vlPosOrColorVSOut[i];
    vlBackColorGSOut = vlBackColorVSOut[i];
