// mocast's entry point: everything goes through the command table in command_table.cpp.
#include "cli/command_table.h"

int main(int argc, char** argv) {
  return mocast::app::runCli(argc, argv);
}
