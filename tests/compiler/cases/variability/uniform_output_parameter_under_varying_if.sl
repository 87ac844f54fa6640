// An output parameter declared uniform cannot be made varying (the renderer reads it as one value
// per instance): assigning it under varying control flow stays an error.
// expect: error 6:23: cannot assign to uniform variable 'flag' under varying control flow
surface uniform_output_parameter_under_varying_if(output uniform float flag = 0)
{
    if (s > 0.5) flag = 1;
    Ci = flag;
}
