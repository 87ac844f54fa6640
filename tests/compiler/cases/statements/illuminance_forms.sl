// illuminance ([category,] P [, axis, angle]) stmt; a category may exclude with "-name".
// check-glsl: vec3 rsl_illumP0 = illuminance_forms_g_P;
// check-glsl-NOT: rsl_illumAxis0
// check-glsl-NEXT: for (int rsl_light0 = 0; rsl_light0 < rsl_lightCount(); ++rsl_light0)
// check-glsl-NOT: rsl_lightInCategory(rsl_light0
// check-glsl: (v_c += illuminance_forms_g_Cl);
// check-glsl: vec3 rsl_illumAxis1 = v_Nf;
// check-glsl-NEXT: float rsl_illumAngle1 = (3.14159274 / 2.0);
// check-glsl: if (rsllighting_inCone(illuminance_forms_g_L, rsl_illumAxis1, rsl_illumAngle1))
// check-glsl: (v_c += (illuminance_forms_g_Cl * vec3(dot(rsl_normalize_v_v(illuminance_forms_g_L), v_Nf))));
// check-glsl: if (rsl_lightInCategory(rsl_light2, {{[0-9]+}}) && rsl_evalLight(rsl_light2,
// check-glsl: vec3 rsl_illumAxis3 = v_Nf;
// check-glsl-NEXT: float rsl_illumAngle3 = rsl_radians_f_f(60.0);
// check-glsl: if (rsl_lightInCategory(rsl_light3, illuminance_forms_p_category) && rsl_evalLight(rsl_light3,
// check-glsl: if (rsllighting_inCone(illuminance_forms_g_L, rsl_illumAxis3, rsl_illumAngle3))
// check-glsl: if (rsl_lightInCategory(rsl_light4, {{[0-9]+}}) && rsl_evalLight(rsl_light4,
// check-glsl: if (rsllighting_inCone(illuminance_forms_g_L, rsl_illumAxis4, rsl_illumAngle4))
// check-glsl: (v_c += (illuminance_forms_g_Cl * illuminance_forms_g_Ol));
// check-glsl-NOT: continue;
surface illuminance_forms(string category = "key")
{
    normal Nf = faceforward(normalize(N), I);
    color c = 0;
    illuminance(P)
        c += Cl;
    illuminance(P, Nf, PI / 2) {
        c += Cl * (normalize(L) . Nf);
    }
    illuminance("specular", P)
        c += Cl;
    illuminance(category, P, Nf, radians(60))
        c += Cl;
    illuminance("-rim", P, Nf, PI / 2)
        c += Cl * Ol;
    Ci = c;
}
