// illuminance is allowed in light shaders too.
// check-glsl: for (int rsl_light0 = 0; rsl_light0 < rsl_lightCount(); ++rsl_light0)
// check-glsl: (v_sum += vec3(1.0));
// check-glsl: illuminance_in_light_g_L = illuminance_in_light_g_Ps - illuminance_in_light_g_P;
// check-glsl: (illuminance_in_light_g_Cl = (vec3(illuminance_in_light_p_intensity) * v_sum));
light illuminance_in_light(float intensity = 1)
{
    color sum = 0;
    illuminance(P) {
        sum += 1;
    }
    illuminate(P) {
        Cl = intensity * sum;
    }
}
