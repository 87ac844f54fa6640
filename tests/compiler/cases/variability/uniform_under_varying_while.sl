// A uniform variable assigned in a while loop whose condition is varying is made varying, with a warning.
// expect: warning 9:11: uniform variable 'n' is assigned under varying control flow: it is made varying
surface uniform_under_varying_while()
{
    uniform float n = 0;
    float x = s;
    while (x < 1) {
        x += 0.25;
        n += 1;
    }
    Ci = x + n;
}
