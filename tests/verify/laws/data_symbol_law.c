/* mintime_law defined as data, not as a function: calling it would jump into a double. Refused
 * as bad input before anything loads the file. */
double mintime_law = 1.0;
