// -U removes a predefined macro: a shader that tests for Aqsis takes its other path.
// args: -U AQSIS -USHADETREE
// check-glsl: void undefine_predefined_body()
// check-glsl-NEXT: {
// check-glsl: (undefine_predefined_g_Ci = vec3(0.0));
#ifdef AQSIS
#error "-U AQSIS was not seen"
#endif

surface undefine_predefined()
{
#ifndef SHADETREE
    Ci = 0;
#endif
}
