// A light with neither illuminate nor solar is an ambient light: it sets Cl directly.
// check-glsl-NOT: ambient_light_lit = true;
// check-glsl: (ambient_light_g_Cl = (vec3(ambient_light_p_intensity) * ambient_light_p_lightcolor));
// check-glsl: (ambient_light_g_Ol = vec3(0.0));
// check-glsl: g.lit = true;
light ambient_light(float intensity = 1; color lightcolor = 1)
{
    Cl = intensity * lightcolor;
    Ol = 0;
}
