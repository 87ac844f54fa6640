// concat, printf, format and match on strings.
// check-dot: [label="concat"
// check-dot-NEXT: [label="base"
// check-dot-NEXT: [label="\"_\""
// check-dot-NEXT: [label="format"
// check-dot: [label="printf"
// check-dot: [label="match"
// check-glsl: int rsl_stringCall[3];
// check-glsl: int v_name = string_functions_rsl_stringCall[0];
// check-glsl: float v_hit = float(string_functions_rsl_stringCall[2]);
surface string_functions(string base = "tile"; float index = 3)
{
    string name = concat(base, "_", format("%f", index), ".tex");
    printf("texture %s, s=%f, P=%p, Cs=%c\n", name, s, P, Cs);
    float hit = match("^tile_[0-9]+", name);
    Ci = hit;
}
