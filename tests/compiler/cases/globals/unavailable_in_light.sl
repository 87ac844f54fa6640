// A light shader has no Cs Os Oi dPdtime, and may not write P or Ci (I and Ns are extensions
// there: extensions_in_light.sl, extensions_in_imager.sl).
// expect: error 11:5: cannot assign to 'P' in a light shader: it is read-only there
// expect: error 12:5: 'Ci' is not available in light shaders
// expect: error 14:14: 'Cs' is not available in light shaders
// expect: error 14:19: 'Os' is not available in light shaders
// expect: error 14:29: 'Oi' is not available in light shaders
// expect: error 14:45: 'dPdtime' is not available in light shaders
light unavailable_in_light()
{
    P = 0;
    Ci = 1;
    illuminate(P) {
        Cl = Cs * Os * comp(Oi, 0) * length(dPdtime);
    }
}
