# Result of a feature selection, published latched for the IRL learner
Header      header                       # stamp: when the selection finished
RewardModel model                        # selected terms with their initial weights, normalizer and names
float64[]   scores                       # F-statistic of each selected term, in model term order
float64[]   expert_feature_expectations  # mu_e, one per selected term, in model term order
