// -D defines a macro (with or without a value) before the file is read.
// args: -DFREQ=8 -D USE_TEXTURE
// check-glsl: (define_from_command_line_g_Ci = (define_from_command_line_site0 = rsl_texture_c_sffk(define_from_command_line_p_map, 0, (define_from_command_line_g_s * 8.0), (define_from_command_line_g_t * 8.0),
#if !defined(FREQ) || FREQ != 8
#error "-DFREQ=8 was not seen"
#endif

surface define_from_command_line(string map = "grid.tex")
{
#if USE_TEXTURE == 1
    Ci = texture(map, s * FREQ, t * FREQ);
#else
    Ci = not_compiled;
#endif
}
