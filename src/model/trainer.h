// Training entry point used by the plugin (see trainer.cpp).
#pragma once

#include "model/model_api.h"
#include "model/train_config.h"

namespace mocast::model {

int runTraining(const TrainRequest& request);

}  // namespace mocast::model
