// SHADETREE, SHADETREE_VERSION and AQSIS are predefined.
// check-glsl: void predefined_macros_body()
// check-glsl-NEXT: {
// check-glsl: (predefined_macros_g_Ci = vec3(1.0));
#if !defined(SHADETREE) || SHADETREE_VERSION < 100
#error "SHADETREE is not predefined"
#endif

surface predefined_macros()
{
#ifdef AQSIS
    Ci = 1;
#else
    Ci = not_compiled;
#endif
}
