// A light asks the surface for its parameters with surface().
// check-glsl: float rsl_surface(int name, inout float v);
// check-glsl: float v_Kd = 1.0;
// check-glsl: rsl_surface({{[0-9]+}}, v_Kd);
// check-glsl: (light_asks_surface_g_Cl = vec3((light_asks_surface_p_intensity * v_Kd)));
light light_asks_surface(float intensity = 1)
{
    float Kd = 1;
    surface("Kd", Kd);
    illuminate(P) {
        Cl = intensity * Kd;
    }
}
