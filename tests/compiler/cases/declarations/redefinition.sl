// Two variables of one name in one scope are an error, with a note at the first. (A variable named
// like a shader parameter is not: parameter_hidden_by_variable.sl.)
// expect: error 8:11: redefinition of 'x'
// expect-text: redefinition.sl:7:11: note: previous definition is here
surface redefinition(float Kd = 1)
{
    float x = 1;
    color x = 0;
    Ci = x * Kd;
}
