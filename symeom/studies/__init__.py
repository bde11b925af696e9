"""Studies: reports built on the library (symbolic models, numerics, analysis).

``html.py`` is a small self-contained HTML page builder any study can use;
``half_car_wings/`` is the thesis Chapter 5 study (``symeom study half-car-wings``).
"""
