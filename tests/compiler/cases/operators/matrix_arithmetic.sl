// Matrices multiply, and divide (multiplying by the inverse); floats scale them; unary - negates.
// check-glsl: mat4 v_c = (v_a * v_b);
// check-glsl: mat4 v_d = (v_a * rslmatrix_inverse(v_b));
// check-glsl: mat4 v_e = (2.0 * v_a);
// check-glsl: mat4 v_f = (v_a * 0.5);
// check-glsl: mat4 v_g = (v_a / 2.0);
// check-glsl: mat4 v_k = (-v_d);
surface matrix_arithmetic()
{
    matrix a = matrix "shader" 1;
    matrix b = matrix(2);
    matrix c = a * b;
    matrix d = a / b;
    matrix e = 2 * a;
    matrix f = a * 0.5;
    matrix g = a / 2;
    matrix k = -d;
    Ci = comp(c, 0, 0) + comp(e * f * g, 1, 1) + comp(k, 3, 3);
}
