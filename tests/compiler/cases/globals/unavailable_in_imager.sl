// An imager shader has no N u I E, and may not write P (s and t are Aqsis's extension there:
// extensions_in_light.sl, extensions_in_imager.sl).
// expect: error 10:22: 'N' is not available in imager shaders
// expect: error 10:27: 'u' is not available in imager shaders
// expect: error 10:38: 'I' is not available in imager shaders
// expect: error 10:49: 'E' is not available in imager shaders
// expect: error 11:5: cannot assign to 'P' in an imager shader: it is read-only there
imager unavailable_in_imager()
{
    float k = length(N) + u + length(I) + xcomp(E);
    P = 0;
    Ci *= k;
}
