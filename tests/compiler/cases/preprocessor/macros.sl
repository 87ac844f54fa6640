// Object-like, function-like and variadic macros, # and ## included.
// check-dot: [label="string label"
// check-dot-NEXT: [label="\"stripes\""
// check-glsl: float v_freq = (4.0 * ((macros_g_s + 1.0) * (macros_g_s + 1.0)));
// check-glsl: int v_label = [[STRIPES:[0-9]+]];
// check-glsl: (macros_g_Ci = (rsl_mix_c_ccf(macros_g_Cs, vec3(1.0), (v_freq / 100.0)) * vec3(rsl_max_f_ffr(rsl_max_f_ffr(macros_g_s, macros_g_t), 0.5))));
// check-glsl: if ((v_label == [[STRIPES]]))
#define FREQ 4
#define SQR(x) ((x) * (x))
#define MIX3(a, b, c) mix(a, b, c)
#define SUM(...) max(__VA_ARGS__)
#define NAME(x) #x
#define GLUE(a, b) a##b

surface macros()
{
    float GLUE(fre, q) = FREQ * SQR(s + 1);
    string label = NAME(stripes);
    Ci = MIX3(Cs, color(1), freq / 100) * SUM(s, t, 0.5);
    if (label == "stripes")
        Oi = 1;
}
