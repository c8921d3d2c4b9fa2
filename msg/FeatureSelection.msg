# Result of a feature selection, published latched for the IRL learner
Header      header                       # stamp: when the selection finished
RewardModel model                        # selected terms with their initial weights, normalizer and names
float64[]   scores                       # F-statistic of each selected term, in model term order
float64[]   expert_feature_expectations  # mu_e, one per selected term, in model term order
float64     expert_mean_length           # mean expert trajectory length (states); IRL gradient scale
string      expectation                  # how mu_e was computed: "sum" (paper), "mean" or "discounted"
uint32      candidates_evaluated         # number of candidate monomials ranked
float64[]   feature_scale                # pooled per-state std of each term (IRL per-feature step scale); empty = none
float64[]   selection_frequency          # bootstrap selection frequency of each term in [0, 1]; empty = not measured
