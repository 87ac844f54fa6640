// s and t in an imager are Aqsis's extension: the pixel's raster position plus 0.5.
// expect: warning 6:31: 's' in an imager shader is an extension of Aqsis: the pixel's raster x plus 0.5
// expect: warning 6:34: 't' in an imager shader is an extension of Aqsis: the pixel's raster y plus 0.5
imager extensions_in_imager()
{
    Ci += (1 - alpha) * color(s, t, 0);
}
