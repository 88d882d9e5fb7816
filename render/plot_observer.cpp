// Slim step records for the plots (see plot_observer.hpp).

#include "lookout/render/plot_observer.hpp"

#include <stdexcept>

namespace lookout::render {

void PlotObserver::begin(const scenarios::EpisodeInfo& info) {
  info_ = info;
  steps_.clear();
}

void PlotObserver::step(const scenarios::StepRecord& record) {
  scenarios::StepRecord slim;
  slim.index = record.index;
  slim.time = record.time;
  slim.robot = record.robot;
  slim.twist = record.twist;
  slim.command = record.command;
  slim.humans = record.humans;
  slim.mode = record.mode;
  slim.planner_ok = record.planner_ok;
  slim.contacts = record.contacts;
  steps_.push_back(std::move(slim));
}

std::vector<std::string> PlotObserver::write(const std::string& dir) const {
  if (steps_.empty()) throw std::logic_error("PlotObserver::write: no step was recorded");
  return writePlots(steps_, info_, dir, formats_, style_);
}

}  // namespace lookout::render
