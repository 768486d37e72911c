"""Shared code for the quicksand reports: loading result files (load), plot style (style),
the numbers the figures show (analysis), the accuracy history (history) and the HTML page (html).

Contract of the inputs: docs/results.md. Everything here runs on Debian's /usr/bin/python3
with numpy, scipy and matplotlib only.
"""
