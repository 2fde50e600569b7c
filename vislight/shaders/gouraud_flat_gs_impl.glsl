    // vislight, Gouraud and flat program: geometry stage (at VTK's Light::Impl tag, vertex i)
    vlPosOrColorGSOut = vlPosOrColorVSOut[i];
    vlBackColorGSOut = vlBackColorVSOut[i];
#ifdef VL_DATA_COLOR_CELL
    vlSpecGSOut = vlSpecVSOut[i];
    vlBackSpecGSOut = vlBackSpecVSOut[i];
#endif
