# On the whole board, with both sizes: "Touch the red square." fits two tokens. The robot does not
# pick one: it says what tells them apart, and touches nothing.
name: token-board-ambiguous
seed: 403
duration: 16
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}
events:
  - {at: 3.0, say: "Touch the red square."}
expect:
  - {within: 16, said: "^I don't know which one you mean by the red square: there is a (small one and a large one|large one and a small one)$"}
  - {never: {touched: [large_red_square]}}
  - {never: {touched: [small_red_square]}}
