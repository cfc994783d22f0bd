# expect: SD201 2:1
from os import path
