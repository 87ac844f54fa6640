// The checker warns of texture options it cannot use, which the emitter then leaves out: a name
// that is not a literal string, and values of the wrong type (sl2glsl --check says so too).
// expect: warning 8:29: the option name of 'texture' is not a literal string; the option is ignored
// expect: warning 9:38: option "blur" takes a float; it is ignored
// expect: warning 10:40: option "filter" takes a string; it is ignored
surface texture_option_checks(string map = "grid.tex"; string opt = "blur")
{
    Ci = texture(map, s, t, opt, 0.1);
    Ci += texture(map, s, t, "blur", "wide");
    Ci += texture(map, s, t, "filter", 2);
}
