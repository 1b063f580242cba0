<map><resolution>0.1</resolution><width>3</width><height>2</height><grid><row>1 2 3</row><row>4 5 6</row><row>7 8 9</row></grid></map>
