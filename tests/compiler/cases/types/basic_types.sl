// Every RSL type: float, string, color, point, vector, normal, matrix, and void for functions.
// check-dot: [label="float f"
// check-dot: [label="string str"
// check-dot: [label="color c"
// check-dot: [label="point p"
// check-dot: [label="vector v"
// check-dot: [label="normal n"
// check-dot: [label="matrix m"
// check-dot: [label="{void settwo|{<p0>output float x|<p1>body}}"
// check-glsl: void basic_types_f_settwo(inout float v_x)
// check-glsl: float v_f = 1.5;
// check-glsl: int v_str = basic_types_p_name;
// check-glsl: vec3 v_c = vec3(1.0, 0.5, 0.25);
// check-glsl: vec3 v_p = vec3(1.0, 2.0, 3.0);
// check-glsl: vec3 v_v = vec3(0.0, 1.0, 0.0);
// check-glsl: vec3 v_n = vec3(0.0, 0.0, 1.0);
// check-glsl: mat4 v_m = mat4(1.0);
// check-glsl: basic_types_f_settwo(v_f);
void settwo(output float x)
{
    x = 2;
}

surface basic_types(string name = "plastic")
{
    float f = 1.5;
    string str = name;
    color c = color(1, 0.5, 0.25);
    point p = point(1, 2, 3);
    vector v = vector(0, 1, 0);
    normal n = normal(0, 0, 1);
    matrix m = matrix(1);
    settwo(f);
    Ci = c * f * (v . n) * comp(m, 0, 0) * xcomp(p);
    if (str == "plastic")
        Oi = Os;
}
