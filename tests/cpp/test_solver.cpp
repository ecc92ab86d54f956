#include "check.hpp"
int main() { return check::report(); }
