"""Scenarios built on the controllers: the peg-in-hole scene and trials, the vision scene and
tracking runs, the whole ``urs6 demo`` and the RCC's free return after a push.

Import the module you need: ``from controllers.scenarios import peg_in_hole``.
"""
