// if/else, while, for, blocks, the empty statement and return in a shader.
// check-glsl: if ((control_flow_g_s > 0.5))
// check-glsl: (v_acc = 1.0);
// check-glsl: else
// check-glsl: if ((control_flow_g_t > 0.5))
// check-glsl: (v_acc = 2.0);
// check-glsl: else
// check-glsl: (v_acc = 3.0);
// check-glsl: while ((v_i < control_flow_p_n))
// check-glsl-NEXT: {
// check-glsl: (v_acc += v_i);
// check-glsl: (v_i += 1.0);
// check-glsl: for (; (v_i < control_flow_p_n); (v_i += 1.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: }
// check-glsl: for (; true; )
// check-glsl: if ((v_acc > 10.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: break;
// check-glsl: float v_local = v_acc;
// check-glsl: (control_flow_g_Ci = vec3(v_local));
// check-glsl: if ((v_acc < 0.0))
// check-glsl-NEXT: {
// check-glsl: return;
// check-glsl-NEXT: }
// check-glsl: (control_flow_g_Oi = vec3(1.0));
surface control_flow(float n = 4)
{
    float i = 0, acc = 0;
    if (s > 0.5)
        acc = 1;
    else if (t > 0.5) {
        acc = 2;
    } else
        acc = 3;
    while (i < n) {
        acc += i;
        i += 1;
    }
    for (i = 0; i < n; i += 1)
        ;
    for (;;) {
        if (acc > 10) break;
        acc += 1;
    }
    {
        float local = acc;
        Ci = local;
    }
    if (acc < 0)
        return;
    Oi = 1;
}
