// The info struct of tests/runtime/value_type_test.cpp's "test_gauge" value type: a value type
// registered by a test alone, declared in every program like the built-in ones.
struct TestGauge {
    float level;  // the gauge's reading, also stored in its 1 x 1 texture
};
