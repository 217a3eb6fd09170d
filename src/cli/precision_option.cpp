// --precision (see precision_option.h).
#include "cli/precision_option.h"

#include <string>

namespace mocast::app {

void addPrecisionOption(CLI::App* cmd, model::Precision& precision) {
  cmd->add_option_function<std::string>(
         "--precision",
         [&precision](const std::string& text) {
           precision = model::parsePrecision(text).value_or(precision);
         },
         std::string(model::kPrecisionHelp) + " (default " +
             std::string(model::precisionName(precision)) + ")")
      ->check([](const std::string& text) {
        return model::parsePrecision(text) ? std::string()
                                           : "must be " + model::kPrecisionNames.choices();
      });
}

}  // namespace mocast::app
