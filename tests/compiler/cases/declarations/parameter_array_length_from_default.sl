// A shader parameter array may take its length from its default (as PRMan allows).
// check-glsl: struct parameter_array_length_Params
// check-glsl: float p_weights[3];
// check-glsl: (parameter_array_length_g_Ci = vec3(parameter_array_length_p_weights[int(0.0)]));
// check-glsl: uniform parameter_array_length_Uniforms
// check-glsl: float p_weights[3];
surface parameter_array_length(float weights[] = {1, 2, 3})
{
    Ci = weights[0];
}
