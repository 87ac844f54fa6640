// __FILE__ and __LINE__ expand to the file name and the line where they are written.
#if __LINE__ != 2
#error "__LINE__ is wrong"
#endif
surface file_and_line()
{
    string file = __FILE__;
    float line = __LINE__;
    if (line == 8 && match("file_and_line", file) == 1)
        Ci = 1;
}

// The checks are at the end, so that the lines above keep their numbers.
// check-dot: [label="string file"
// check-dot-NEXT: [label="\"{{.*}}preprocessor/file_and_line.sl\""
// check-glsl: float v_line = 8.0;
// check-glsl: if (((v_line == 8.0) && (float(file_and_line_rsl_stringCall[0]) == 1.0)))
