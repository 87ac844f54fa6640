// A surface shader reads Cs Os P dPdu dPdv N Ng u v du dv s t E I ncomps time dtime dPdtime,
// L Cl Ol inside illuminance, and writes Ci Oi (and P N, to bump).
// check-glsl: struct surface_globals_Globals
// check-glsl-NEXT: {
// check-glsl-NEXT: vec3 Cs;
// check-glsl-NEXT: vec3 Os;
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
// check-glsl-NEXT: vec3 E;
// check-glsl-NEXT: vec3 I;
// check-glsl-NEXT: vec3 Ci;
// check-glsl-NEXT: vec3 Oi;
// check-glsl-NEXT: float ncomps;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: float dtime;
// check-glsl-NEXT: vec3 dPdtime;
// check-glsl-NEXT: };
// check-glsl: (v_c += ((surface_globals_g_Cl * surface_globals_g_Ol) * vec3(dot(rsl_normalize_v_v(surface_globals_g_L), rsl_normalize_n_n(surface_globals_g_N)))));
// check-glsl: int rsl_sample = int(gl_GlobalInvocationID.x);
// check-glsl: surface_globals_shade(g, p);
// check-glsl-NEXT: rsl_out[rsl_outBase + 0] = g.P[0];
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
