"""The files runs and rules write, and every read of them verified.

provenance          seals (run.json) and stamps (<file>.origin.json); a rule's code version
moments             moments.txt, what in.hcs reduced, verified line by line
rebuilt_collisions  the collisions one by one, rebuilt from the contact dump (collisions.csv.gz)
tables              timeseries.csv and ensemble.csv read back verified (stamp and content)
columns             how the tables' columns are spelled
fourier_shells, homogeneity   the Fourier modes in.hcs reduces and what they say
"""
