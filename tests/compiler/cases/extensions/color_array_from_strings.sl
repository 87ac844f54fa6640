// Arrays of colors next to arrays of strings initialized with string lists (palettes).
// check-glsl: struct color_array_from_strings_Params
// check-glsl-NEXT: {
// check-glsl-NEXT: int p_names[3];
// check-glsl-NEXT: vec3 p_palette[3];
// check-glsl-NEXT: int p_pick;
// check-glsl: if ((color_array_from_strings_p_names[int(v_i)] == color_array_from_strings_p_pick))
// check-glsl: (v_c = color_array_from_strings_p_palette[int(v_i)]);
surface color_array_from_strings(string names[3] = {"red", "green", "blue"};
                                 color palette[3] = {color(1, 0, 0), color(0, 1, 0), color(0, 0, 1)};
                                 string pick = "green")
{
    uniform float i;
    color c = 0;
    for (i = 0; i < 3; i += 1)
        if (names[i] == pick)
            c = palette[i];
    Ci = c;
}
