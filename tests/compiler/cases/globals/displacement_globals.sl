// A displacement shader reads P dPdu dPdv N Ng I E u v du dv s t ncomps time dtime and writes P N.
// check-glsl: struct displacement_globals_Globals
// check-glsl-NEXT: {
// check-glsl-NEXT: vec3 P;
// check-glsl-NEXT: vec3 dPdu;
// check-glsl-NEXT: vec3 dPdv;
// check-glsl-NEXT: vec3 N;
// check-glsl-NEXT: vec3 Ng;
// check-glsl-NEXT: float u;
// check-glsl-NEXT: float v;
// check-glsl-NEXT: float du;
// check-glsl-NEXT: float dv;
// check-glsl-NEXT: float s;
// check-glsl-NEXT: float t;
// check-glsl-NEXT: vec3 E;
// check-glsl-NEXT: vec3 I;
// check-glsl-NEXT: float ncomps;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: float dtime;
// check-glsl-NEXT: };
// check-glsl: displacement_globals_shade(g, p);
// check-glsl-NEXT: rsl_out_P = g.P;
// check-glsl-NEXT: rsl_out_N = g.N;
displacement displacement_globals(float Km = 0.1)
{
    vector d = dPdu + dPdv + Ng + I + E;
    float f = u + v + du + dv + s + t + ncomps + time + dtime;
    P += Km * f * normalize(N) * length(d);
    N = calculatenormal(P);
}
