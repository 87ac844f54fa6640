// A displacement shader reads P dPdu dPdv N Ng I E u v du dv s t ncomps time dtime and writes P N.
// check-glsl: struct displacement_globals_Globals
// check-glsl-next: {
// check-glsl-next: vec3 P;
// check-glsl-next: vec3 dPdu;
// check-glsl-next: vec3 dPdv;
// check-glsl-next: vec3 N;
// check-glsl-next: vec3 Ng;
// check-glsl-next: float u;
// check-glsl-next: float v;
// check-glsl-next: float du;
// check-glsl-next: float dv;
// check-glsl-next: float s;
// check-glsl-next: float t;
// check-glsl-next: vec3 E;
// check-glsl-next: vec3 I;
// check-glsl-next: float ncomps;
// check-glsl-next: float time;
// check-glsl-next: float dtime;
// check-glsl-next: };
// check-glsl: displacement_globals_shade(g, p);
// check-glsl-next: rsl_out_P = g.P;
// check-glsl-next: rsl_out_N = g.N;
displacement displacement_globals(float Km = 0.1)
{
    vector d = dPdu + dPdv + Ng + I + E;
    float f = u + v + du + dv + s + t + ncomps + time + dtime;
    P += Km * f * normalize(N) * length(d);
    N = calculatenormal(P);
}
