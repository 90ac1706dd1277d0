# A robot that localises and reports its pose but never moves (an obstacle).
controller: stopped
