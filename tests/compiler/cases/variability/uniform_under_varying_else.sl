// The else branch of a varying if is varying control flow too, also inside a nested uniform if:
// a uniform variable assigned there is made varying, with a warning.
// expect: warning 12:15: uniform variable 'a' is assigned under varying control flow: it is made varying
// expect-text: note: the condition is varying here
surface uniform_under_varying_else(float Kd = 1)
{
    uniform float a = 0;
    if (s > 0.5)
        Ci = 1;
    else {
        if (Kd > 0)
            a = 1;
    }
    Ci = a;
}
