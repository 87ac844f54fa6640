// printf takes %f for floats, %p for point-likes, %c for colors and %s for strings.
// check-dot: [label="printf"
// check-dot-NEXT: [label="\"%s: s=%f P=%p N=%p Cs=%c\\n\""
// check-dot-NEXT: [label="label"
// check-dot-NEXT: [label="s"
// check-dot-NEXT: [label="P"
// check-dot-NEXT: [label="N"
// check-dot-NEXT: [label="Cs"
// check-glsl: int rsl_stringCall[1];
surface printf_formats(string label = "probe")
{
    printf("%s: s=%f P=%p N=%p Cs=%c\n", label, s, P, N, Cs);
    Ci = Cs;
}
