  // vislight, Gouraud and flat program: vertex stage (inserted at VTK's Light::Impl tag)
  {
    // VTK's view-space position to camera-relative world space (see phong_vs_impl.glsl)
    vec3 vlPos = (vlViewToRel * vertexVCVSOutput).xyz;
    vec3 n = vlNormalMatrix * normalMC;
    // front: lit with the normal; back: with the negated normal when two-sided, else
    // with the normal too (one-sided GL lights a back face as its front)
#ifdef VL_DATA_COLOR
    vec3 adF, spF, adB, spB;
    vlShadeParts(n, vlPos, adF, spF);
    vlShadeParts(vlTwoSided > 0.5 ? -n : n, vlPos, adB, spB);
#ifdef VL_DATA_COLOR_CELL
    // the cell's colour is applied per fragment (gouraud_flat_fs_impl.glsl)
    vec3 c = adF;
    vec3 b = adB;
    vlSpec = spF;
    vlBackSpec = spB;
#else
    // Gouraud lights each vertex with its own colour, as fixed-function GL's
    // COLOR_MATERIAL does: VTK's vertex colour, or its colour texture at the vertex
#ifdef VL_DATA_COLOR_TEXTURE
    vec3 vlVertexColor = textureLod(colortexture, colorTCoord, 0.0).rgb;
#else
    vec3 vlVertexColor = scalarColor.rgb;
#endif
    vec3 c = vlWithColor(adF, spF, vlVertexColor);
    vec3 b = vlWithColor(adB, spB, vlVertexColor);
    c = vlModel == 3 ? c : clamp(c, 0.0, 1.0);
    b = vlModel == 3 ? b : clamp(b, 0.0, 1.0);
#endif
#else
    vec3 c = vlShade(n, vlPos);
    vec3 b = vlShade(vlTwoSided > 0.5 ? -n : n, vlPos);
    // fixed-function OpenGL clamps vertex colours; the lecture interpolates raw brightness
    c = vlModel == 3 ? c : clamp(c, 0.0, 1.0);
    b = vlModel == 3 ? b : clamp(b, 0.0, 1.0);
#endif
    vlPosOrColor = vlInterp == 1 ? c : vlPos;
    vlBackColor = b;
  }
