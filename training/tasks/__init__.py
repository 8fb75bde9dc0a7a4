"""Training tasks: each supplies reset, goal, evaluate and fallen as small functions of
arrays, and the environment does the rest."""
