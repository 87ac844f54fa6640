// A uniform variable assigned under varying control flow is made varying, with a warning (PRMan,
// BMRT and aqsl accept it).
// expect: warning 9:15: uniform variable 'count' is assigned under varying control flow: it is made varying
// expect-text: note: the condition is varying here
surface uniform_under_varying_if()
{
    uniform float count = 0;
    if (s > 0.5)
        count = 1;
    if (count > 0)   /* a uniform condition: fine */
        count = 2;
    Ci = count;
}
