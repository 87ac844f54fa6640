// printf takes %f for floats, %p for point-likes, %c for colors and %s for strings.
// check-dot: [label="printf"
// check-dot-next: [label="\"%s: s=%f P=%p N=%p Cs=%c\\n\""
// check-dot-next: [label="label"
// check-dot-next: [label="s"
// check-dot-next: [label="P"
// check-dot-next: [label="N"
// check-dot-next: [label="Cs"
// check-glsl: int rsl_stringCall[1];
surface printf_formats(string label = "probe")
{
    printf("%s: s=%f P=%p N=%p Cs=%c\n", label, s, P, N, Cs);
    Ci = Cs;
}
