// Aqsis's bake(name, s, t, value) appends to a file for a later texture: accepted for every value
// type, with a warning that nothing is written here.
// expect: warning 7:5: 'bake' needs a baking pass, which this renderer does not have: it writes nothing
// expect: warning 8:5: 'bake' needs a baking pass, which this renderer does not have: it writes nothing
surface bake_values()
{
    bake("occlusion.bake", s, t, 0.5);
    bake("colour.bake", s, t, Cs);
    Ci = Cs;
}
