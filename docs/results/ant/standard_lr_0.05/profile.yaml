description: "Ant lever (issue 24): the reward step at a quarter of the standard scale"
base: standard
irl: {learning_rate: 0.05}
