// texture3d and bake3d read and write point clouds, with channel name, value pairs. There is no
// baking pass here: each call is a warning, texture3d returns 0 and bake3d writes nothing.
// expect: warning 9:19: 'texture3d' needs a baking pass, which this renderer does not have: it writes or reads nothing and returns 0
// expect: warning 11:5: 'bake3d' needs a baking pass, which this renderer does not have: it writes or reads nothing and returns 0
surface point_clouds(string cloud = "radiance.ptc")
{
    color rad = 0;
    normal Nn = normalize(N);
    float found = texture3d(cloud, P, Nn, "_radiance", rad);
    color c = Cs * diffuse(Nn);
    bake3d(cloud, "_radiance", P, Nn, "_radiance", c);
    Ci = found > 0 ? rad : c;
}
