/* ramp: a gentle unlit ramp along s, for telling constant from smooth shading interpolation. */
surface ramp()
{
    Oi = Os;
    Ci = Os * color(0.5 + 0.1 * s, 0.5, 0.5);
}
