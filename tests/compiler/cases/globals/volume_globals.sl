// A volume shader reads P I E Ci Oi ncomps time dtime and writes Ci Oi.
// check-glsl: struct volume_globals_Globals
// check-glsl-NEXT: {
// check-glsl-NEXT: vec3 P;
// check-glsl-NEXT: vec3 E;
// check-glsl-NEXT: vec3 I;
// check-glsl-NEXT: vec3 Ci;
// check-glsl-NEXT: vec3 Oi;
// check-glsl-NEXT: float ncomps;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: float dtime;
// check-glsl-NEXT: };
// check-glsl: volume_globals_shade(g, p);
// check-glsl-NEXT: rsl_out[rsl_outBase + 0] = g.Ci[0];
// check-glsl: rsl_out[rsl_outBase + 3] = g.Oi[0];
volume volume_globals(float density = 0.2; color fogcolor = 0.5)
{
    float d = 1 - exp(-length(I) * density);
    d *= 1 + 0 * (ncomps + time + dtime + xcomp(P) + xcomp(E));
    Ci = mix(Ci, fogcolor, d);
    Oi = mix(Oi, color(1), d);
}
