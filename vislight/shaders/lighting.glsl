// vislight: the lighting equations, shared by the vertex and the fragment stage.
//
// Same formulas as vislight/lighting.py (the numpy reference), per RGB channel, in
// camera-relative world space (world axes, origin at the eye: small numbers, so float32
// stays precise for objects far from the world origin):
//
//   lambert, phong, blinn-phong:
//     I = Ia*ka + Id*kd*max(n.l, 0) + Is*ks*S
//     S = max(r.v, 0)^shininess * [n.l > 0],   r = reflect(-l, n)      (phong)
//     S = max(n.h, 0)^shininess * [n.l > 0],   h = normalize(l + v)    (blinn-phong)
//   lecture (the lecture's vertex shader, flaws included):
//     b = dot(normalize(light - p), n)        n not re-normalised, b not clamped
//     I = (0.5*b + 0.5*max(dot(reflect(-l, n), c), 0)^8) * kd
//
// The uniforms are declared by VTK (custom uniforms, at the CustomUniforms::Dec tag):
//   int  vlModel        0 lambert, 1 phong, 2 blinn-phong, 3 lecture
//   int  vlInterp       0 flat, 1 vertex (Gouraud), 2 fragment (Phong shading)
//   vec3 vlTerms        1 or 0 for the ambient, diffuse and specular terms
//   vec4 vlLight        xyz: camera-relative position (w = 1) or unit direction of travel (w = 0)
//   vec3 vlIa, vlId, vlIs, vlKa, vlKd, vlKs;  float vlShininess
//   float vlRenormalize  1: re-normalise n (always, but for the transform lab's
//                        "inverse-transpose-unnormalized" experiment, 0)

vec3 vlSafeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

vec3 vlToLight(vec3 p)
{
  return vlLight.w > 0.5 ? vlSafeNormalize(vlLight.xyz - p) : -vlLight.xyz;
}

// n: the normal (as given), p: the camera-relative position. Returns the unclamped sum;
// the three terms are written to amb, dif and spe.
//
// Written without branches: a software rasteriser (llvmpipe) runs both sides of a branch,
// so the models share one reflect and one pow, and the results are selected.
vec3 vlShade(vec3 n, vec3 p, out vec3 amb, out vec3 dif, out vec3 spe)
{
  bool lecture = vlModel == 3;
  vec3 l = vlToLight(p);
  vec3 v = vlSafeNormalize(-p);
  // the lecture uses n with the length the matrix gave it, and so does the transform
  // lab's "inverse transpose without re-normalisation" (vlRenormalize = 0)
  n = (lecture || vlRenormalize < 0.5) ? n : vlSafeNormalize(n);
  float ndl = dot(n, l);
  float rv = dot(reflect(-l, n), v);
  float c = vlModel == 2 ? dot(n, vlSafeNormalize(l + v)) : rv;
  float s = pow(max(c, 0.0), lecture ? 8.0 : vlShininess);
  if (lecture)
  {
    amb = vec3(0.0);
    dif = vlTerms.y * 0.5 * ndl * vlKd;   // not clamped: negative on the dark side
    spe = vlTerms.z * 0.5 * s * vlKd;
  }
  else
  {
    amb = vlTerms.x * vlIa * vlKa;
    dif = vlTerms.y * vlId * vlKd * max(ndl, 0.0);
    spe = vlTerms.z * vlIs * vlKs * ((vlModel > 0 && ndl > 0.0) ? s : 0.0);
  }
  return amb + dif + spe;
}
