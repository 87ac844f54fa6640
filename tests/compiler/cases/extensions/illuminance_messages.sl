// PRMan's illuminance takes "send:light:" and "receive:light:" name, value pairs after the position.
// check-glsl: vec3 rsl_illumP0 = illuminance_messages_g_P;
// check-glsl-NOT: rsl_illumAxis0
// check-glsl: for (int rsl_light0 = 0;
// check-glsl: (v_c += illuminance_messages_g_Cl);
// check-glsl: vec3 rsl_illumAxis1 = illuminance_messages_g_N;
// check-glsl-NEXT: float rsl_illumAngle1 = (3.14159274 / 2.0);
// check-glsl: if (rsl_lightInCategory(rsl_light1, {{[0-9]+}}) && rsl_evalLight(rsl_light1,
// check-glsl: (v_c += (illuminance_messages_g_Cl * vec3((1.0 - v_shadowed))));
surface illuminance_messages(float Kd = 1)
{
    color c = 0;
    float shadowed = 0;
    illuminance(P, "send:light:Kd", Kd) {
        c += Cl;
    }
    illuminance("key", P, N, PI / 2, "receive:light:shadowed", shadowed) {
        c += Cl * (1 - shadowed);
    }
    Ci = c;
}
