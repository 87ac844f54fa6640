// An imager shader reads P Ci Oi alpha ncomps time dtime and writes Ci Oi alpha.
// check-glsl: struct imager_globals_Globals
// check-glsl-NEXT: {
// check-glsl-NEXT: vec3 P;
// check-glsl-NEXT: vec3 Ci;
// check-glsl-NEXT: vec3 Oi;
// check-glsl-NEXT: float alpha;
// check-glsl-NEXT: float ncomps;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: float dtime;
// check-glsl-NEXT: };
// check-glsl: imager_globals_shade(g, p);
// check-glsl-NEXT: rsl_out[rsl_outBase + 0] = g.Ci[0];
// check-glsl: rsl_out[rsl_outBase + 3] = g.Oi[0];
// check-glsl: rsl_out[rsl_outBase + 6] = g.alpha;
imager imager_globals(color background = 0)
{
    float k = 1 + 0 * (ncomps + time + dtime + xcomp(P));
    Ci += (1 - alpha) * background * k;
    Oi = 1;
    alpha = 1;
}
