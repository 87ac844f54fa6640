// A shader body's variable named like one of its parameters (aqsl accepts it) is a warning, and
// the variable hides the parameter from there on; a second one is still a redefinition.
// expect: warning 8:11: variable 'Kd' has the name of a parameter of shader 'parameter_hidden_by_variable'; it hides the parameter from here on (as aqsl accepts it)
// expect: error 9:11: redefinition of 'Kd'
// expect-text: note: the parameter is declared here
surface parameter_hidden_by_variable(float Kd = 1)
{
    float Kd = 2;
    float Kd = 3;
    Ci = Kd;
}
