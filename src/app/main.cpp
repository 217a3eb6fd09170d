// mocast's entry point: everything goes through the command table in cli.cpp.
#include "app/cli.h"

int main(int argc, char** argv) {
  return mocast::app::runCli(argc, argv);
}
