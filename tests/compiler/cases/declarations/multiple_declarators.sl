// One declaration may declare several variables, with and without initializers and arrays.
// check-dot: [label="{surface multiple_declarators|{<p0>float a|<p1>float b|<p2>color c1|<p3>color c2|<p4>body}}"
// check-glsl: float v_x = 0.0;
// check-glsl-NEXT: float v_y = 2.0;
// check-glsl-NEXT: float v_z[3] = float[3](1.0, 2.0, 3.0);
// check-glsl: float v_u1 = 1.0;
// check-glsl-NEXT: float v_u2 = 0.0;
// check-glsl: (v_x = ((multiple_declarators_p_a + multiple_declarators_p_b) + v_u1));
surface multiple_declarators(float a = 1, b = 2; color c1 = 0, c2 = 1)
{
    float x, y = 2, z[3] = {1, 2, 3};
    uniform float u1 = 1, u2;
    x = a + b + u1;
    u2 = 3;
    Ci = c1 + c2 * (x + y + z[2] + u2);
}
