// vislight: the lighting equations, shared by the vertex and the fragment stage.
//
// OpenGL's fixed-function lighting (OpenGL 2.1, section 2.14.1), the same formulas as
// vislight/core/lighting.py (the numpy reference), per RGB channel, in camera-relative world
// space (world axes, origin at the eye: small numbers, so float32 stays precise for objects
// far from the world origin):
//
//   lambert, phong, blinn-phong:
//     I   = e + Ga*ka + sum_i f_i * (Ia_i*ka + Id_i*kd*max(n.l_i, 0) + Is_i*ks*S_i)
//     f_i = spot_i / (kc + kl*d + kq*d^2)     (directional lights: kc = 1, kl = kq = 0)
//     spot_i = max(-l_i.s_i, 0)^exponent inside the cone, 0 outside (no cone: 1)
//     S = max(r.v, 0)^shininess * [n.l > 0],   r = reflect(-l, n)      (phong)
//     S = max(n.h, 0)^shininess * [n.l > 0],   h = normalize(l + v)    (blinn-phong)
//   lecture (the lecture's vertex shader, flaws included, summed over the lights):
//     b = dot(normalize(light - p), n)        n not re-normalised, b not clamped
//     I = sum_i f_i * (0.5*b + 0.5*max(dot(reflect(-l, n), c), 0)^8) * kd
//
// The uniforms are declared by VTK (custom uniforms, at the CustomUniforms::Dec tag):
//   int  vlModel        0 lambert, 1 phong, 2 blinn-phong, 3 lecture
//   int  vlInterp       0 flat, 1 vertex (Gouraud), 2 fragment (Phong shading)
//   vec3 vlTerms        1 or 0 for the ambient (with emission), diffuse and specular terms
//   int  vlLightCount   the enabled lights (0..8), packed at the front of the arrays:
//   mat4 vlLightGeom[8] columns: [0] xyz camera-relative position (w = 1), or the unit
//                       direction to the light (w = 0); [1] xyz spot axis (unit), w cos(cutoff)
//                       (-2: no cone); [2] kc, kl, kq, spot exponent
//   mat4 vlLightColor[8] columns: [0] Ia, [1] Id, [2] Is (xyz); all 1 for the lecture model,
//                       which ignores the lights' colours (one select fewer per light)
//   vec4 vlViewer       w = 1: a local viewer (v = normalize(eye - p)); w = 0: xyz is v
//   vec3 vlEmission, vlGlobalAmbient, vlKa, vlKd, vlKs;  float vlShininess
//   float vlRenormalize  1: re-normalise n (always, but for the transform lab's
//                        "inverse-transpose-unnormalized" experiment, 0)
//
// Light 0 is lit outside the loop, the others in a loop to the uniform count; the body
// has no branch (a software rasteriser,
// llvmpipe, runs both sides of every branch): the models share one reflect and one pow.

vec3 vlSafeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return len2 > 1e-30 ? v * inversesqrt(len2) : vec3(0.0);
}

// Light i's share at p (n, v as vlShade has them): added to sa, sd, ss (before the
// material's coefficients).
void vlAddLight(int i, vec3 n, vec3 p, vec3 v, bool lecture, bool blinn, float shininess,
                float specOn, inout vec3 sa, inout vec3 sd, inout vec3 ss)
{
  mat4 g = vlLightGeom[i];
  vec3 toL = g[0].xyz - g[0].w * p;
  float d2 = dot(toL, toL);
  float inv = inversesqrt(max(d2, 1e-30));
  vec3 l = toL * inv;
  float d = d2 * inv;
  float cs = -dot(l, g[1].xyz);
  float spot = cs >= g[1].w ? pow(max(cs, 1e-30), g[2].w) : 0.0;
  float f = spot / (g[2].x + d * (g[2].y + d * g[2].z));
  float ndl = dot(n, l);
  float c = blinn ? dot(n, vlSafeNormalize(l + v)) : dot(reflect(-l, n), v);
  float s = pow(max(c, 0.0), shininess) * ((lecture || ndl > 0.0) ? specOn : 0.0);
  // the lecture does not clamp n.l (and ignores the lights' colours: Python uploads 1s)
  float dn = lecture ? ndl : max(ndl, 0.0);
  mat4 k = vlLightColor[i];
  sa += f * k[0].xyz;
  sd += (f * dn) * k[1].xyz;
  ss += (f * s) * k[2].xyz;
}

// n: the normal (as given), p: the camera-relative position. Returns the unclamped sum;
// the three terms are written to amb (emission included), dif and spe.
vec3 vlShade(vec3 n, vec3 p, out vec3 amb, out vec3 dif, out vec3 spe)
{
  bool lecture = vlModel == 3;
  bool blinn = vlModel == 2;
  // the lecture uses n with the length the matrix gave it, and so does the transform
  // lab's "inverse transpose without re-normalisation" (vlRenormalize = 0)
  n = (lecture || vlRenormalize < 0.5) ? n : vlSafeNormalize(n);
  vec3 v = vlViewer.w > 0.5 ? vlSafeNormalize(-p) : vlViewer.xyz;
  float shininess = lecture ? 8.0 : vlShininess;
  float specOn = vlModel > 0 ? 1.0 : 0.0;
  vec3 sa = vec3(0.0), sd = vec3(0.0), ss = vec3(0.0);
  // a do-while: llvmpipe tests a loop's condition at its end, so a for loop would run
  // its body once more with every lane masked off (measured: one light cost as two).
  // With no light on, slot 0 holds zero colours and adds nothing.
  int i = 0;
  do
  {
    vlAddLight(i, n, p, v, lecture, blinn, shininess, specOn, sa, sd, ss);
    ++i;
  } while (i < vlLightCount);
  if (lecture)
  {
    amb = vec3(0.0);
    dif = vlTerms.y * 0.5 * sd * vlKd;   // not clamped: negative on the dark side
    spe = vlTerms.z * 0.5 * ss * vlKd;
  }
  else
  {
    amb = vlTerms.x * (vlEmission + (vlGlobalAmbient + sa) * vlKa);
    dif = vlTerms.y * sd * vlKd;
    spe = vlTerms.z * ss * vlKs;
  }
  return amb + dif + spe;
}
