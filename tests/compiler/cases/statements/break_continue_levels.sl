// break n and continue n leave or continue the n-th enclosing loop.
// check-glsl: bool [[BREAK_FOR:rsl_break[0-9]+]] = false;
// check-glsl-NEXT: for (; (v_i < 4.0); (v_i += 1.0))
// check-glsl: bool [[BREAK_WHILE:rsl_break[0-9]+]] = false;
// check-glsl-NEXT: bool [[CONTINUE_WHILE:rsl_continue[0-9]+]] = false;
// check-glsl-NEXT: while ((v_j < 4.0))
// check-glsl: for (; (v_k < 4.0); (v_k += 1.0))
// check-glsl: if ((v_k == 1.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: continue;
// check-glsl: if ((v_k == 2.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: { [[CONTINUE_WHILE]] = true; break; }
// check-glsl: if ((((v_i + v_j) + v_k) > 6.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: { [[BREAK_FOR]] = true; break; }
// check-glsl: if ((v_j > 2.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: { [[BREAK_WHILE]] = true; break; }
// check-glsl: (v_acc += 1.0);
// check-glsl-NEXT: }
// check-glsl-NEXT: if ([[BREAK_FOR]]) break;
// check-glsl-NEXT: if ([[BREAK_WHILE]]) break;
// check-glsl-NEXT: if ([[CONTINUE_WHILE]]) { [[CONTINUE_WHILE]] = false; continue; }
// check-glsl-NEXT: }
// check-glsl-NEXT: }
// check-glsl-NEXT: if ([[BREAK_FOR]]) break;
// check-glsl: if ((v_acc > 20.0))
// check-glsl-NEXT: {
// check-glsl-NEXT: break;
surface break_continue_levels()
{
    float i, j, k, acc = 0;
    for (i = 0; i < 4; i += 1) {
        j = 0;
        while (j < 4) {
            j += 1;
            for (k = 0; k < 4; k += 1) {
                if (k == 1) continue;
                if (k == 2) continue 2;
                if (i + j + k > 6) break 3;
                if (j > 2) break 2;
                acc += 1;
            }
        }
        if (acc > 20) break 1;
    }
    Ci = acc;
}
