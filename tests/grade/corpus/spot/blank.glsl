    float f = 1.0;
