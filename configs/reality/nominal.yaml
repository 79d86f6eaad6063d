# The training simulator as it is: the policy's own env behind DDS.
description: "nominal: the env the controller was trained on, ideal link"
