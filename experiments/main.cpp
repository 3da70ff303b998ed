// voxlab: the batch experiment driver. `voxlab run CONFIG…`, `voxlab check CONFIG…`,
// `voxlab stages`, `voxlab describe NAME`, `voxlab merge --out DIR SHARD…`.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli.h"

int main(int argc, char** argv) { return voxlab::driver::cliMain(argc, argv, std::cout, std::cerr); }
