# expect: SD201 2:1
import os
