// A global a shader type lacks is an error also in a function it calls, with a note at the shader.
// expect: error 7:17: 'Cs' is not available in imager shaders
// expect: error 7:26: 'u' is not available in imager shaders
// expect-text: note: in shader 'global_through_function', which calls 'coverage'
float coverage()
{
    return comp(Cs, 0) * u;
}

surface uses_it() { Ci = coverage(); }

imager global_through_function() { Ci *= coverage(); }
