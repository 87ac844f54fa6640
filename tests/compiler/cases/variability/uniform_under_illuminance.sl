// The body of illuminance is varying control flow (which lights reach a point varies): a uniform
// variable assigned there is made varying, with a warning.
// expect: warning 11:17: uniform variable 'nlights' is assigned under varying control flow: it is made varying
// expect-text: note: the body of 'illuminance' is varying control flow
surface uniform_under_illuminance()
{
    uniform float nlights = 0;
    color c = 0;
    illuminance(P) {
        c += Cl;
        nlights += 1;
    }
    Ci = c / max(nlights, 1);
}
