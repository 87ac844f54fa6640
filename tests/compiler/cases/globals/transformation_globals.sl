// A transformation shader (deprecated) reads and writes P.
// check-glsl: struct transformation_globals_Globals
// check-glsl-NEXT: {
// check-glsl-NEXT: vec3 P;
// check-glsl-NEXT: float time;
// check-glsl-NEXT: };
// check-glsl: (transformation_globals_g_P += (vec3(0.0, (transformation_globals_p_amount * rsl_xcomp_f_p(transformation_globals_g_P)), 0.0) + vec3((0.0 * transformation_globals_g_time))));
// check-glsl: transformation_globals_shade(g, p);
// check-glsl-NEXT: rsl_out_P = g.P;
transformation transformation_globals(float amount = 0.1)
{
    P += vector(0, amount * xcomp(P), 0) + 0 * time;
}
