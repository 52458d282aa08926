#pragma once
// Parsing of the run-selection flags shared by train, ablate and eval.
#include <string>
#include <vector>

namespace otec::app {

// "42-46" or "42,43,45" → seeds; throws InputError naming --seeds.
std::vector<int> parse_seeds(const std::string& text);
// "ppo,ppo_ewc" → methods; throws InputError naming --methods.
std::vector<std::string> parse_methods(const std::string& text, const std::vector<std::string>& known);
// "T1,T2" → names.
std::vector<std::string> split_list(const std::string& text);

}  // namespace otec::app
