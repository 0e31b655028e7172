// The storage contract's test (c_api_storage.c) compiled as C++: a C++ host sees the same.
#include "c_api_storage.c"
