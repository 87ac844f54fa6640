// illuminate (P [, axis, angle]) and solar ([axis, angle]) in light shaders.
// check-glsl: illuminate_forms_g_L = illuminate_forms_g_Ps - illuminate_forms_p_from;
// check-glsl-NEXT: if (true)
// check-glsl: (illuminate_forms_g_Cl = vec3((illuminate_forms_p_intensity / dot(illuminate_forms_g_L, illuminate_forms_g_L))));
// check-glsl: illuminate_forms_g_L = illuminate_forms_g_Ps - illuminate_forms_p_from;
// check-glsl-NEXT: if (rsllighting_inCone(illuminate_forms_g_L, illuminate_forms_p_dir, rsl_radians_f_f(30.0)))
// check-glsl: (illuminate_forms_g_Cl += vec3(illuminate_forms_p_intensity));
// check-glsl: illuminate_forms_g_L = -illuminate_forms_g_N;
// check-glsl: (illuminate_forms_g_Cl += vec3(0.100000001));
// check-glsl: illuminate_forms_g_L = illuminate_forms_p_dir;
// check-glsl: (illuminate_forms_g_Cl += vec3(0.200000003));
// check-glsl: g.lit = illuminate_forms_lit;
light illuminate_forms(float intensity = 1; point from = point "shader" (0, 0, 0);
                       vector dir = vector(0, 0, 1))
{
    illuminate(from) {
        Cl = intensity / (L . L);
    }
    illuminate(from, dir, radians(30)) {
        Cl += intensity;
    }
    solar() {
        Cl += 0.1;
    }
    solar(dir, 0) {
        Cl += 0.2;
    }
}
