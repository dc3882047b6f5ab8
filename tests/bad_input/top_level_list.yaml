# expect: expected a map of scenario keys at the top level, found a list of 2 items
# at: 3:1
- duration: 10
- dt: 0.2
