// Globals other renderers give where the RISpec does not: s and t in an imager (Aqsis: the pixel's
// raster position plus 0.5), Ns and I in a light. Each is accepted with a warning that says whose
// extension it is and what it holds here.
// expect: warning 8:34: 'I' in a light shader is an extension that aqsl accepts (Aqsis leaves it 0): here, the direction from the eye to the point being lit (Ps - E)
// expect: warning 8:49: 'Ns' in a light shader is an extension of Aqsis: the normal of the point being lit (the illuminance loop's axis, else the surface's N)
light extensions_in_light()
{
    solar() { Cl = abs(normalize(I) . normalize(Ns)); }
}
