// #if, #ifdef, #ifndef, #elif, #else and defined() choose the text that is compiled.
// check-glsl: (conditionals_g_Ci = rsl_noise_c_p((conditionals_g_P * vec3(4.0))));
#define QUALITY 2
#define USE_NOISE

#if QUALITY > 2
#error "not this branch"
#elif QUALITY == 2 && defined(USE_NOISE)
#define OCTAVES 4
#else
#error "nor this one"
#endif

#ifndef OCTAVES
#error "OCTAVES is defined above"
#endif

surface conditionals()
{
#ifdef USE_NOISE
    Ci = noise(P * OCTAVES);
#else
    Ci = undeclared_if_compiled;
#endif
}
