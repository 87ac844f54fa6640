// illuminance is allowed in volume shaders (to sample lights along the ray).
// check-glsl: for (int rsl_light0 = 0; rsl_light0 < rsl_lightCount(); ++rsl_light0)
// check-glsl: (v_lights += 1.0);
// check-glsl: (illuminance_in_volume_g_Ci = rsl_mix_c_ccf(illuminance_in_volume_g_Ci, vec3((v_lights * illuminance_in_volume_p_density)), illuminance_in_volume_p_density));
volume illuminance_in_volume(float density = 0.1)
{
    float lights = 0;
    illuminance(P) {
        lights += 1;
    }
    Ci = mix(Ci, color(lights * density), density);
}
