// pluginlib exports of the four scorers (plugins.xml, library go2_frontier_scorers).
#include <pluginlib/class_list_macros.hpp>

#include "go2_frontier/information_gain_scorer.h"
#include "go2_frontier/nearest_frontier_scorer.h"
#include "go2_frontier/risk_aware_scorer.h"
#include "go2_frontier/situation_aware_scorer.h"

PLUGINLIB_EXPORT_CLASS(go2_frontier::NearestFrontierScorer, go2_frontier::FrontierScorer)
PLUGINLIB_EXPORT_CLASS(go2_frontier::InformationGainScorer, go2_frontier::FrontierScorer)
PLUGINLIB_EXPORT_CLASS(go2_frontier::RiskAwareScorer, go2_frontier::FrontierScorer)
PLUGINLIB_EXPORT_CLASS(go2_frontier::SituationAwareScorer, go2_frontier::FrontierScorer)
