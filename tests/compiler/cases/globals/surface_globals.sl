// A surface shader reads Cs Os P dPdu dPdv N Ng u v du dv s t E I ncomps time dtime dPdtime,
// L Cl Ol inside illuminance, and writes Ci Oi (and P N, to bump).
// check-glsl: struct surface_globals_Globals
// check-glsl-next: {
// check-glsl-next: vec3 Cs;
// check-glsl-next: vec3 Os;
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
// check-glsl-next: vec3 E;
// check-glsl-next: vec3 I;
// check-glsl-next: vec3 Ci;
// check-glsl-next: vec3 Oi;
// check-glsl-next: float ncomps;
// check-glsl-next: float time;
// check-glsl-next: float dtime;
// check-glsl-next: vec3 dPdtime;
// check-glsl-next: };
// check-glsl: (v_c += ((surface_globals_g_Cl * surface_globals_g_Ol) * vec3(dot(rsl_normalize_v_v(surface_globals_g_L), rsl_normalize_n_n(surface_globals_g_N)))));
// check-glsl: int rsl_sample = int(gl_GlobalInvocationID.x);
// check-glsl: surface_globals_shade(g, p);
// check-glsl-next: rsl_out[rsl_outBase + 0] = g.P[0];
// check-glsl: rsl_out[rsl_outBase + 3] = g.N[0];
// check-glsl: rsl_out[rsl_outBase + 6] = g.Ci[0];
// check-glsl: rsl_out[rsl_outBase + 9] = g.Oi[0];
surface surface_globals()
{
    color c = Cs * Os;
    vector d = dPdu + dPdv + dPdtime + I;
    float f = u + v + du + dv + s + t + ncomps + time + dtime;
    point p = P + E + N + Ng;
    illuminance(P) {
        c += Cl * Ol * (normalize(L) . normalize(N));
    }
    P += normalize(N) * 0.01;
    N = calculatenormal(P);
    Ci = c * f * xcomp(p) * length(d);
    Oi = Os;
}
