// A light shader reads P dPdu dPdv N Ng u v du dv s t L Ps E ncomps time dtime and writes Cl Ol.
// check-glsl: struct light_globals_Globals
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
// check-glsl-next: vec3 L;
// check-glsl-next: vec3 Cl;
// check-glsl-next: vec3 Ol;
// check-glsl-next: vec3 Ps;
// check-glsl-next: vec3 E;
// check-glsl-next: float ncomps;
// check-glsl-next: float time;
// check-glsl-next: float dtime;
// check-glsl-next: bool lit;
// check-glsl: light_globals_shade(g, p);
// check-glsl-next: rsl_out[rsl_outBase + 0] = g.L[0];
// check-glsl: rsl_out[rsl_outBase + 3] = g.Cl[0];
// check-glsl: rsl_out[rsl_outBase + 6] = g.Ol[0];
light light_globals()
{
    vector d = dPdu + dPdv + N + Ng;
    float f = u + v + du + dv + s + t + ncomps + time + dtime;
    point p = P + E;
    illuminate(p) {
        Cl = f * length(d) / (L . L) * distance(Ps, P);
        Ol = 1;
    }
}
