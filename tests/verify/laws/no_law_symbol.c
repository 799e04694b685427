/* A library that does not define mintime_law: loading it is bad input naming the symbol. */
int not_a_law(void) { return 0; }
