// The bodies of illuminate and solar are varying control flow too: a uniform variable assigned
// there is made varying, with a warning.
// expect: warning 12:13: uniform variable 'lit' is assigned under varying control flow: it is made varying
// expect: warning 15:13: uniform variable 'sun' is assigned under varying control flow: it is made varying
// expect-text: note: the body of 'solar' is varying control flow
light uniform_under_illuminate(float intensity = 1)
{
    uniform float lit = 0;
    uniform float sun = 0;
    illuminate(P) {
        Cl = intensity;
        lit = 1;
    }
    solar() {
        sun = 2;
    }
}
