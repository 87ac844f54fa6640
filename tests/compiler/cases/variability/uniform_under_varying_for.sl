// A uniform counter of a for loop whose condition is varying is assigned under varying control flow:
// it is made varying, with a warning (the fBm loops of Advanced RenderMan's noise header count so).
// expect: warning 8:30: uniform variable 'i' is assigned under varying control flow: it is made varying
surface uniform_under_varying_for()
{
    uniform float i;
    float acc = 0;
    for (i = 0; i < s * 4; i += 1)
        acc += i;
    Ci = acc;
}
