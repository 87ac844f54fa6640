/* Moves P along N by a wave of s and t with peaks of Km, then recomputes N:
   the displacement of the crack test. */
displacement inflate(float Km = 0.1; float freq = 7;)
{
    float h = 0.5 + 0.25 * sin(2 * PI * freq * s) + 0.25 * sin(2 * PI * freq * t);
    P = P + Km * h * normalize(N);
    N = calculatenormal(P);
}
