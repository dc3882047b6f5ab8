# expect: expected a map of scenario keys at the top level, found "a scenario"
# at: 3:1
a scenario
