// A light shader reads P dPdu dPdv N Ng u v du dv s t L Ps E ncomps time dtime and writes Cl Ol.
// check-glsl: struct light_globals_Globals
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
// check-glsl-NEXT: vec3 L;
// check-glsl-NEXT: vec3 Cl;
// check-glsl-NEXT: vec3 Ol;
// check-glsl-NEXT: vec3 Ps;
// check-glsl-NEXT: vec3 E;
// check-glsl-NEXT: float ncomps;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: float dtime;
// check-glsl-NEXT: bool lit;
// check-glsl: light_globals_shade(g, p);
// check-glsl-NEXT: rsl_out[rsl_outBase + 0] = g.L[0];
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
